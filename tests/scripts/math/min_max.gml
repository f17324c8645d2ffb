% min and max of two numbers
3 7 min = 3 7 max = 2.5 1 min = -1 -2 max = 1.5 2 max type =
% expect: 3
% expect: 7
% expect: 1
% expect: -1
% expect: integertype
