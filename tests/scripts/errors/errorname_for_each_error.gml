% $error /errorname names each kind of error caught by stopped
[ {pop} {1 "a" add} {[1] 5 get} {nosuch} {1 0 div} {]} {exit} {(0,0,0) normalize} {end} ]
{ stopped pop $error /errorname get = clear } forall
% expect: stackunderflow
% expect: typecheck
% expect: rangecheck
% expect: undefined
% expect: undefinedresult
% expect: unmatchedmark
% expect: invalidexit
% expect: undefinedresult
% expect: dictstackunderflow
