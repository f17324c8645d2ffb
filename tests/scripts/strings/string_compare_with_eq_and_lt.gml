% strings compare by content
"abc" "abc" eq = "abc" "ABC" eq = "abc" "b" lt = "abc" 3 string eq =
% expect: true
% expect: false
% expect: true
% expect: false
