% -e code runs before the script, in the same dictionaries
% args: -e "/pre 5 def" -e "/pre2 pre 1 add def"
pre pre2 add =
% expect: 11
