% normalize scales to length 1
(3,0,4) normalize == (0,5) normalize == (1,1,1) normalize abs 1 sub abs 1e-12 lt =
% expect: (0.6,0,0.8)
% expect: (0,1)
% expect: true
