# expect: <root>
- name: t
