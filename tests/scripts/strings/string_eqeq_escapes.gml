% == writes strings in double quotes with escapes, so they read back
"a\"b" == "x\\y" == "n\nl" == "t\tt" == "" ==
% expect: "a\"b"
% expect: "x\\y"
% expect: "n\nl"
% expect: "t\tt"
% expect: ""
