% literal names inside are not bound
{/add} bind 0 get type =
% expect: nametype
