% an operator prints as --name-- with == and as its name with =
/add load == /add load =
% expect: --add--
% expect: add
