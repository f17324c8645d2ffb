% the source must fit
"abc" 2 "xy" putinterval
% expect error: rangecheck in 'putinterval'
