% loop.gml: a long for loop doing integer arithmetic.
0 1 1 100000000 { add } bind for =
