% definitions stay from one line to the next
% mode: repl
% stdin: /sq {dup mul} def
% stdin: 7 sq
% expect: stack: 49
