% load fetches the value without executing it
/p {1 2 add} def /p load == /p load exec =
% expect: {1 2 add}
% expect: 3
