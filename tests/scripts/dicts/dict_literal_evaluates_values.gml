% the values inside << >> are computed
<< /sum 1 2 add /list [1 2] >> dup /sum get = /list get ==
% expect: 3
% expect: [1 2]
