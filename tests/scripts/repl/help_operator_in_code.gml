% help is also an operator taking a name, usable inside code
% mode: repl
% stdin: /dup help
% expect: dup  a → a a
% expect:   Duplicates the top value.  [stack]
