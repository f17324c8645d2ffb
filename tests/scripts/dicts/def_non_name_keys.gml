% any value but null can be a key
/d 5 dict def d 1 "int" put d true "bool" put d (1,2) "vec" put d 1 get = d true get = d (1,2) get =
% expect: int
% expect: bool
% expect: vec
