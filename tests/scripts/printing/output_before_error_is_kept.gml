% what was printed before an error is written out
"first" = "second" = 1 0 div "never" =
% expect: first
% expect: second
% expect error: undefinedresult in 'div'
