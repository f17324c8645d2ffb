% astore needs as many values as the array is long
1 2 3 array astore
% expect error: stackunderflow in 'astore'
