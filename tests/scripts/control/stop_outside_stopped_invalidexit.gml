% stop with no enclosing stopped ends the script with an error; nothing after it runs
% (PostScript leaves this to the implementation; Ghostscript's job server ends the file quietly)
"before" = stop "after" =
% expect: before
% expect error: invalidexit in 'stop'
