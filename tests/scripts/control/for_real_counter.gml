% a real init or increment makes the counter real
0 0.5 2 {=} for 1.0 1 2 {type =} for
% expect: 0.0
% expect: 0.5
% expect: 1.0
% expect: 1.5
% expect: 2.0
% expect: realtype
% expect: realtype
