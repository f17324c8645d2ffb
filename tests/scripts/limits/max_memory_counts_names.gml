% names are never freed, so --max-memory counts them: a loop making a new name each turn
% stops with VMerror (it grew without bound before)
% args: --max-memory 16
/b 20 string def
0 { 1 add dup b cvs cvn pop } loop
% expect error: VMerror in 'cvn'
% expect stderr: --max-memory
