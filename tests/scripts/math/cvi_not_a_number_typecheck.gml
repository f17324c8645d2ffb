% a string that does not read as a number: Ghostscript reports typecheck
"abc" cvi
% expect error: typecheck in 'cvi'
