% a loop on the chain is listed too
/f {1 0 div} def
[1 2] {f 0 pop} forall
% expect error: undefinedresult in 'div'
% expect stderr: in 'f' at
% expect stderr: in 'forall' loop
