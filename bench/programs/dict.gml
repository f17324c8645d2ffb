% dict.gml: def and lookup inside begin/end.
/d 100 dict def
0 1 9000000 { d begin /x exch def /y x 2 mul def y pop end } for
d /y get =
