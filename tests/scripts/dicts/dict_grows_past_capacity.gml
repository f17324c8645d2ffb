% a dictionary grows as needed past its initial size
/d 1 dict def 1 1 100 {d exch dup put} for d length = d 77 get =
% expect: 100
% expect: 77
