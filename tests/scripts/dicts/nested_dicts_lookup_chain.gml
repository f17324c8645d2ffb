% lookups go through the dictionary stack, innermost first
/a 1 def /b 1 def
1 dict begin /b 2 def
  1 dict begin /c 3 def a b c end
end pstack
% expect: 3
% expect: 2
% expect: 1
