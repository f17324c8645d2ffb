% help NAME prints the operator's stack effect and doc
% mode: repl
% stdin: help add
% expect: add  a b → a+b
% expect:   Adds numbers, or vectors component-wise; a scalar broadcasts over a vector.  [math]
