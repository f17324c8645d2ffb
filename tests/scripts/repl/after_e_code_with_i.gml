% -i drops into the REPL with the stack and definitions left by -e code
% mode: repl
% args: -e "/k 10 def 1 2" -i
% stdin: add k mul
% expect: stack: 30
