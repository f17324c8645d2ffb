% sin and cos in degrees, at special angles and others
[ 0 30 45 60 90 120 135 150 180 210 225 270 300 330 360 390 -30 -90 -180 720 1e3 ] {
  dup sin == cos ==
} forall
[ 0.5 12.25 -45.5 89.9 ] { dup sin == cos == } forall
30 sin type == 0 cos type ==
% sin^2 + cos^2 = 1
37 sin dup mul 37 cos dup mul add 1 sub abs 1e-5 lt =
