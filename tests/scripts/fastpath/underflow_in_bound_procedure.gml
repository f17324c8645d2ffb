% dup, exch, pop and index on too few operands in a bound procedure: stackunderflow
{ {exch} bind exec } stopped = clear { {pop} bind exec } stopped = clear { 1 {5 index} bind exec } stopped = count =
% expect: true
% expect: true
% expect: true
% expect: 2
