(1,2,3) (4,5,6) add (1,2) 2 mul (3,4) abs (1,0,0) (0,1,0) cross (1,2,3) (4,5,6) mul
(1,2,3) normalize (1,2,3) (4,5,6) dist (1,2,3) getX (1,2,3) getY (1,2,3) getZ
(1,2,3) 9 putX (1,2) 9 putY (1,2,3) 9 putZ 1 2 vector2 1 2 3 vector3 (1,2,3) (1,1,1) dot
(1e300,1e300,1e300) (1e300,1e300,1e300) mul (0,0,0) normalize (1,2) (1,2,3) add
pstack
