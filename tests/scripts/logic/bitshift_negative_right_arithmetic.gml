% shifting a negative integer right keeps its sign, as Ghostscript does: -8 -1 bitshift is -4
-8 -1 bitshift = -1 -3 bitshift = -16 -2 bitshift =
% expect: -4
% expect: -1
% expect: -4
