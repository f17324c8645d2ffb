% double-quoted strings know \n \t \" and \\
"a\tb" print "|" = "say \"hi\"" = "back\\slash" = "two\nlines" =
% expect: a	b|
% expect: say "hi"
% expect: back\slash
% expect: two
% expect: lines
