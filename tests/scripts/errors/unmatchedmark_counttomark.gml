% counttomark with no mark
1 2 3 counttomark
% expect error: unmatchedmark in 'counttomark'
