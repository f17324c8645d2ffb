% erode trims the carved pieces back so that they stay 0.5 away from the cube.
"cube.inc" run
[ [(0.5,0.5,-2) (0.5,0.5,3)] ] lines unitcube carve unitcube 0.5 erode
segments { aload pop exch getZ 100 mul round cvi == getZ 100 mul round cvi == } forall
% expect: -200
% expect: -50
% expect: 150
% expect: 300
