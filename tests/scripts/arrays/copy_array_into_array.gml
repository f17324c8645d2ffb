% src dst copy copies into dst and returns the filled part of dst, which shares dst's storage
/d [0 0 0 0 0] def [1 2 3] d copy dup == 0 9 put d ==
% expect: [1 2 3]
% expect: [9 2 3 0 0]
