% begin pushes a dictionary on the dictionary stack; end pops it, uncovering the outer binding
/x 1 def 5 dict begin /x 2 def x = end x =
% expect: 2
% expect: 1
