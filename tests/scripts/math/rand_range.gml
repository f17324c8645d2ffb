% rand stays in 0 .. 2^31-2
7 srand true 1000 { rand dup 0 ge exch 2147483646 le and and } repeat =
% expect: true
