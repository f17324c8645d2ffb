% at the limit clip works as usual
% args: --max-struts 2000
[ 0 1 1999 { 0.001 mul 0 0 vector3 (0,0,1) ray } for ] (0,0,0) (1,1,1) clip length =
% expect: 1001
