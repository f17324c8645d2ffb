% a bound procedure holds operators, which == prints as --name--
{1 2 add dup} bind ==
% expect: {1 2 --add-- --dup--}
