[1 [2 [3 [4 [5]]]] "s" /n (1,2) {p q}] dup length 1 2 3 3 array astore aload
10 array 0 7 put [1 2 3] 0 2 getinterval [1 2 3] [4 5 6] concat
5 array dup 1 [9 9] putinterval [1 2 3] 3 array copy {1 2} {3} concat bind
[ 1 2 ] ] [ ( ] 1000000000000 array 2 array -1 get
