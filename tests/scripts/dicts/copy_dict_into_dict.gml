% copy of a dictionary adds its entries to the destination
<< /a 1 >> << /b 2 >> copy dup /a known = dup /b known = length =
% expect: true
% expect: true
% expect: 2
