% aload pushes every element and then the array itself
[1 2 3] aload pstack
% expect: [1 2 3]
% expect: 3
% expect: 2
% expect: 1
