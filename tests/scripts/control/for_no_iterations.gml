% when the start is already past the limit, the body never runs
1 1 0 {"never" =} for 0 -1 1 {"never" =} for count =
% expect: 0
