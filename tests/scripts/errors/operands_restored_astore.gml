% astore with too few values keeps everything
{1 2 3 array astore} stopped pstack
% expect: true
% expect: [null null null]
% expect: 2
% expect: 1
