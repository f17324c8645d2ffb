% a dictionary that grows counts against --max-memory (a loop of puts grew to gigabytes before)
% args: --max-memory 16
/d 10 dict def
0 { 1 add dup d exch 1 put } loop
% expect error: VMerror in 'put'
% expect stderr: --max-memory
