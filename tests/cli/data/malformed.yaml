case:
  name: broken
time: [1, 2
