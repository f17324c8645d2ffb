% = with nothing to print
=
% expect error: stackunderflow in '='
