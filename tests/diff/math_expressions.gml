% arithmetic in small numeric programs: polynomials, roots, series
% Horner evaluation of 2x^3 - 6x^2 + 2x - 1
/poly { /x exch def [ 2 -6 2 -1 ] 0 exch { exch x mul add } forall } def
[ -2 -1 0 1 2 3 0.5 ] { poly == } forall
% roots of a x^2 + b x + c
/roots { /c exch def /b exch def /a exch def
  b b mul 4 a c mul mul sub /disc exch def
  disc 0 lt { "none" = } {
    b neg disc sqrt add 2 a mul div ==
    b neg disc sqrt sub 2 a mul div == } ifelse } def
1 -3 2 roots 1 2 5 roots 2 0 -8 roots 1 -2 1 roots
% a series for e and pi
0 1 1 12 { 1 1 1 4 -1 roll { mul } for 1 exch div add } for 1 add ==
/s 0 def 0 1 2000 { /k exch def /s s k 2 mod 0 eq { 1 } { -1 } ifelse 2 k mul 1 add div add def } for s 4 mul ==
% Newton's method for the square root of 2
1.0 10 { dup 2 exch div add 2 div } repeat ==
% degrees and radians
/rad { 3.14159265 mul 180 div } def 180 rad == 90 rad sin ==
% integer mean and variance
/xs [ 2 4 4 4 5 5 7 9 ] def
0 xs { add } forall xs length div dup == /mean exch def
0 xs { mean sub dup mul add } forall xs length div sqrt ==
% distance between points with atan for the heading
3 4 dup mul exch dup mul add sqrt == 4 3 atan == -4 -3 atan ==
% mixed integer and real arithmetic keeps integers integral
7 2 idiv 2 mul 7 2 mod add == 7 2 div 2 mul == 10 3 mod 1.5 mul ==
