% after a caught error the operands of the failing operator are back on the stack
{"abc" 1 5 getinterval} stopped pstack
% expect: true
% expect: 5
% expect: 1
% expect: "abc"
