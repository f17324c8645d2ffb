% the text must fit in the string
123456 3 string cvs
% expect error: rangecheck in 'cvs'
