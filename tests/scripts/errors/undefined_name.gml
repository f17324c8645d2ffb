% executing a name that is not defined; the report names it
1 2 nosuchname
% expect error: undefined
% expect stderr: 'nosuchname' is not defined
