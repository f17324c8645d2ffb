% recursive factorial; 20! still fits in 64 bits, 21! becomes a real
/fact { dup 1 le { pop 1 } { dup 1 sub fact mul } ifelse } def
5 fact = 10 fact = 20 fact = 21 fact dup type = 51090942171709440000.0 eq =
% expect: 120
% expect: 3628800
% expect: 2432902008176640000
% expect: realtype
% expect: true
