% a key that is not there is undefined
<< /a 1 >> .b
% expect error: undefined
% expect stderr: 'b'
