% after 1 srand, rand gives the Park-Miller sequence (as Ghostscript)
1 srand rand = rand = rand =
% expect: 16807
% expect: 282475249
% expect: 1622650073
