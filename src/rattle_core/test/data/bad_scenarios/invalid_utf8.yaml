# expect: <encoding>
name: iss_ÿþ_default
