% vectors print as (x,y) and (x,y,z) with both = and ==
(1,2) = (1.5,-2,0) == (0.1,2e3,-7) ==
% expect: (1,2)
% expect: (1.5,-2,0)
% expect: (0.1,2000,-7)
