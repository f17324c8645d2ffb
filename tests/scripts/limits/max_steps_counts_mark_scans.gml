% counttomark charges a step per value it passes: counting to a mark under a stack that grows
% by a value each turn passes 100 000 steps long before 100 000 turns
% args: --max-steps 100000
mark 1 1 20000 { counttomark pop } for
% expect error: limitcheck
% expect stderr: --max-steps=100000
