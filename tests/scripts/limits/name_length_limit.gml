% a name may have up to 1023 characters, as in Ghostscript
1023 string cvn length =
1024 string cvn
% expect: 1023
% expect error: limitcheck in 'cvn'
% expect stderr: over the limit of 1023
