% help of a defined name shows what it is defined as
% mode: repl
% stdin: /x 5 def
% stdin: help x
% stdin: help nothing_here
% expect: x is defined as 5
% expect: 'nothing_here' is neither an operator nor defined
