target_sources(occusim PRIVATE airbag.c)
target_sources(occusim PRIVATE outline.c)
