% a lattice over --max-struts is refused by clip before it is clipped: the count, the limit, what to change (exit 2)
% args: --max-struts 1000
[ 0 1 1999 { 0 0 vector3 (0,0,1) ray } for ] (0,0,0) (1,1,1)
{ clip } stopped = $error /errorname get = count =
clip
% expect: true
% expect: limitcheck
% expect: 3
% expect error: limitcheck in 'clip'
% expect stderr: the lattice would have 2,000 struts, over the limit of 1,000
% expect stderr: -D cell=
% expect stderr: --max-struts
% exit: 2
