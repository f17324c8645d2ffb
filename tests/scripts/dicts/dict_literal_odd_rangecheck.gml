% << >> needs key value pairs
<< /a 1 /b >>
% expect error: rangecheck in '>>'
