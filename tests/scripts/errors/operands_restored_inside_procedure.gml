% what the procedure pushed before the failing operator stays; the failing operator's operands too
/f {10 20 "x" 5 div} def {f} stopped pstack
% expect: true
% expect: 5
% expect: "x"
% expect: 20
% expect: 10
