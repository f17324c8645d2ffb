% an error caught by stopped charges 100 steps (it costs about 400 plain steps' time): a
% thousand of them pass 100 000 steps
% args: --max-steps 100000
0 0 1 999 { pop { 1 0 idiv } stopped { pop pop 1 add } if } for =
% expect error: limitcheck
% expect stderr: --max-steps=100000
