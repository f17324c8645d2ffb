% -o sets outdir
% args: -o /tmp
outdir =
% expect: /tmp
