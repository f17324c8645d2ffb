% a vector operator with a wrong operand keeps it
{(1,2) getZ} stopped pstack clear {(1,2,3) (1,2) cross} stopped pstack
% expect: true
% expect: (1,2)
% expect: true
% expect: (1,2)
% expect: (1,2,3)
