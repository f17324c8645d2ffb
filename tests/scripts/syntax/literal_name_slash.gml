% /name pushes a literal name without looking it up
/undefined_here == /add type =
% expect: /undefined_here
% expect: nametype
