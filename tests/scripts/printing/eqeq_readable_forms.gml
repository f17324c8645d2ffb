% == writes the form that reads back
42 == -1.5 == true == "text" == /name == /exe cvx == null ==
% expect: 42
% expect: -1.5
% expect: true
% expect: "text"
% expect: /name
% expect: exe
% expect: null
