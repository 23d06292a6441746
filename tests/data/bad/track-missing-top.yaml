state: nothing else
