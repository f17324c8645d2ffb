% repeat runs the body n times; 0 times is allowed
3 {"x" =} repeat 0 {"y" =} repeat 1 5 {2 mul} repeat =
% expect: x
% expect: x
% expect: x
% expect: 32
