% where finds the innermost definition
/v 1 def /inner 1 dict def inner begin /v 2 def /v where pop inner eq = end /v where pop userdict eq =
% expect: true
% expect: true
