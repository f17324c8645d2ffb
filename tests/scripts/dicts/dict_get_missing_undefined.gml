% get of a missing key is undefined
<< /a 1 >> /b get
% expect error: undefined in 'get'
