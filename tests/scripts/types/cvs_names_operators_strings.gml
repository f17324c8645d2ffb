% names and operators give their text, strings themselves
/nm 5 string cvs == /add load 10 string cvs == "xy" 10 string cvs ==
% expect: "nm"
% expect: "add"
% expect: "xy"
