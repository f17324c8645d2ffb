% strings compare by their text, and a string equals a name with the same text
"abc" "abc" eq = "abc" "abd" eq = "abc" /abc eq = /abc /abc eq = "" "" eq =
% expect: true
% expect: false
% expect: true
% expect: true
% expect: true
