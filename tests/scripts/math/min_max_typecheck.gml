% min takes numbers only
1 "2" min
% expect error: typecheck in 'min'
