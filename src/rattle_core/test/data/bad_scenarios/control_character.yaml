# expect: <encoding>
name: tx
