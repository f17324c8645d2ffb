% a string element must be 0..255
"abc" 0 256 put
% expect error: rangecheck in 'put'
