% clipmeshkeep keeps what lies past the plane within a kept strut (radius + 0.15 of its axis):
% the unit cube cut at z = 0.3 with a strut along its axis of radius 1 is kept whole, its four top
% corners past the plane; a strut holding one top corner alone leaves the surface there, so the
% cube is cut as clipmesh cuts it; an unset radius is refused.
"cube.inc" run
unitcube (0,0,0.3) (0,0,1) plane [ [ (0.5,0.5,0) (0.5,0.5,1) 1 1 ] ] lines clipmeshkeep
dup /kept_past get == /keep_failed get == dup meshinfo /closed get == volume 1000 mul round cvi ==
unitcube (0,0,0.3) (0,0,1) plane [ [ (1,1,1) (1,1,1.1) 0.1 0.1 ] ] lines clipmeshkeep
/keep_failed get == volume 1000 mul round cvi ==
{ unitcube (0,0,0.3) (0,0,1) plane [ [ (0,0,0) (0,0,1) ] ] lines clipmeshkeep } stopped == clear
% expect: 4
% expect: false
% expect: true
% expect: 1000
% expect: true
% expect: 300
% expect: true
