% undef removes a key; removing a missing key is no error
/d << /a 1 /b 2 >> def d /a undef d /a known = d length = d /zzz undef d length =
% expect: false
% expect: 1
% expect: 1
