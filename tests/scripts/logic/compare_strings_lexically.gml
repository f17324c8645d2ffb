% strings compare byte by byte; a prefix is smaller
"abc" "abd" lt = "b" "abc" gt = "abc" "abc" ge = "ab" "abc" lt = "B" "a" lt = "" "a" le =
% expect: true
% expect: true
% expect: true
% expect: true
% expect: true
% expect: true
