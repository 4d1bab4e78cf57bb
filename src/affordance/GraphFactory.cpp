// placeholder: implemented in issue 6
