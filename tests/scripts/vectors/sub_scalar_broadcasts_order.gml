% broadcasting keeps the operand order: v s sub is v-s, s v sub is s-v
(1,2,3) 1 sub == 1 (1,2,3) sub ==
% expect: (0,1,2)
% expect: (0,-1,-2)
