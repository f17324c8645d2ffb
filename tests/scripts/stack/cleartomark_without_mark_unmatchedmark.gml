% cleartomark with no mark on the stack is unmatchedmark
1 2 cleartomark
% expect error: unmatchedmark in 'cleartomark'
