% << >> builds a dictionary; get and put read and write entries
<< /a 1 /b 2 >> dup /a get = dup /c 3 put dup length = /c get =
% expect: 1
% expect: 3
% expect: 3
