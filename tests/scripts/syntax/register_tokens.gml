% !x and :x are register tokens; they print as themselves inside a procedure
{!x :x} dup == 0 get type =
% expect: {!x :x}
% expect: registertype
