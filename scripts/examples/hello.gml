% hello.gml: a first GML program: numbers, vectors, a recursive procedure, registers, a loop.
% Run: gmlrun scripts/examples/hello.gml

"GML says hello." =

% Vectors broadcast over scalars; mul of two vectors is the dot product.
(1,2,3) 2 mul ==
(1,0,0) (0,1,0) cross ==

% A recursive procedure, bound so that operator names are looked up once.
/fib { dup 2 lt {} { dup 1 sub fib exch 2 sub fib add } ifelse } bind def
"fib(20) = " print 20 fib =

% Registers are local to the procedure that opens them with usereg.
/hypot { usereg !b !a :a :a mul :b :b mul add sqrt } def
"hypot(3,4) = " print 3 4 hypot =

% The corners of a unit cube, as vectors.
[ 0 1 1 { /x exch def 0 1 1 { /y exch def 0 1 1 { /z exch def x y z vector3 } for } for } for ]
"cube corners: " print length =
