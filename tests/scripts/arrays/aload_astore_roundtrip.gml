% aload then astore puts the same values back
[5 6 7] aload pop 3 array astore ==
% expect: [5 6 7]
