% flush writes out what was printed so far; output order is kept
"a" print flush "b" = flush
% expect: ab
