% //name is replaced by its value when the procedure is read
/x 5 def /p {//x x} def /x 6 def /p load == p pstack
% expect: {5 x}
% expect: 6
% expect: 5
