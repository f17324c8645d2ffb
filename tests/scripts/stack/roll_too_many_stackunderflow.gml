% rolling more values than the stack holds is a stackunderflow (as Ghostscript)
1 2 3 5 1 roll
% expect error: stackunderflow in 'roll'
