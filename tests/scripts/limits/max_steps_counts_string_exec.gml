% executing a string copies it (it may change while it runs), which charges a step per 64 bytes
% like any allocation: this loop ran past 6 GB and the step limit before
% args: --max-steps 100000 --max-memory 64
500000 string cvx { dup exec } loop
% expect error: limitcheck
% expect stderr: --max-steps=100000
