% index deeper than the stack is a stackunderflow (as Ghostscript)
1 2 5 index
% expect error: stackunderflow in 'index'
