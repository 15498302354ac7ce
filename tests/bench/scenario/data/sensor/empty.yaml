# Bad sensor model: nothing but this comment.
