% putZ needs a 3D vector
(1,2) 3 putZ
% expect error: typecheck in 'putZ'
