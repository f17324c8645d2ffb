% if and ifelse in a bound procedure still check their operands
/f { 1 {2} {3} ifelse } bind def f
% expect error: typecheck
% expect stderr: in 'ifelse'
