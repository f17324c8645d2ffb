% == of procedures and arrays writes their contents; inside a procedure [ and ] are
% executable names, so they print spaced, as Ghostscript prints them
{1 2 add /x "s" [3]} == [1.5 {2}] == {[1 2]} 0 get ==
% expect: {1 2 add /x "s" [ 3 ]}
% expect: [1.5 {2}]
% expect: [
