% countdictstack grows by one for each begin and shrinks with end
countdictstack 1 dict begin 1 dict begin countdictstack exch sub = end end countdictstack
1 dict begin countdictstack end exch sub =
% expect: 2
% expect: 1
