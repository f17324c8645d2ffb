% deeply nested procedures and arrays are read and built without trouble
{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{1}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}} pop
[] 100000 {1 array astore} repeat length =
% expect: 1
