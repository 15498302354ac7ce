# Bad scenario: a stray comma before the first key (a flow entry outside any flow).
,name: bad
