% :x of a procedure runs it
{usereg {dup mul} !sq 3 :sq :sq} exec =
% expect: 81
