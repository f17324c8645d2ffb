% -Dname=value without a space works too
% args: -Dwidth=12.5
/width 30 default width = width type =
% expect: 12.5
% expect: realtype
