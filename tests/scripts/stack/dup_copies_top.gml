% dup pushes a second copy of the top value
"s" 7 dup pstack
% expect: 7
% expect: 7
% expect: "s"
