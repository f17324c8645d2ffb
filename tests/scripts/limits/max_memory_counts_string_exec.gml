% the copy a running string makes counts against --max-memory: a 1 MB string that runs itself
% keeps a copy alive at each level, so 16 MB stop it (before, the copies went uncounted)
% args: --max-memory 16
/s 1000000 string def
s 0 "s cvx exec" putinterval
s cvx exec
% expect error: VMerror
% expect stderr: --max-memory
