% a procedure is an array: put changes what it does
/p {1 2 add} def /p load 2 /mul load put p =
% expect: 2
