# Hand labels of the page types (docs/hag-format.md "Page types") of the three real manuals in
# /work/shared/manuals (the manuals themselves are copyrighted and are never copied into the project;
# these labels are our own work). {file name: {page number (1-based, as in the PDF): type}}.
#
# Only the English pages are labelled: the real-page accuracy of bench/bench_page_types.py is over
# them (the pages `mage collect --language en` keeps). Every page was labelled by reading its text layer.
# A page that mixes types is labelled by its dominant content (the larger share of its text); a comment
# says so and names the other type. Types the HAG format has no slot for: a table of contents is
# labelled `cover` (the generated manuals print the contents on the cover), a back cover with addresses
# is `cover`, and a warranty or service page at the end is `specifications` (the closing reference pages).

coffee_machine_delonghi_esam3300_en_fr_es_it.pdf:
  # The 22 pages are the English (US) booklet; only the title page (2) is in four languages.
  1: cover                    # back cover printed first: distributor addresses and phone numbers
  2: cover                    # title page in EN/FR/ES/IT, model and electrical rating
  3: product_overview         # the appliance drawing, letter callouts only
  4: cover                    # table of contents
  5: safety                   # short cord instructions, important safeguards
  6: product_overview         # description of the appliance and of the control panel (lettered/numbered keys)
  7: installation             # mixed: safety warnings (first ~45%) and installation (the rest)
  8: installation             # preparing the machine: filling tank and bean container, first use
  9: operating_instructions   # preparing coffee from beans
  10: operating_instructions  # notes on making coffee
  11: operating_instructions  # mixed: notes on use, then adjusting the coffee grinder (a setting)
  12: operating_instructions  # espresso with pre-ground coffee, hot water
  13: operating_instructions  # cappuccino with steam
  14: cleaning_maintenance    # end of frother cleaning, cleaning and maintenance
  15: cleaning_maintenance    # cleaning the infuser
  16: cleaning_maintenance    # infuser notes, descaling
  17: cleaning_maintenance    # descaling (rinse), setting the water hardness for the descale warning
  18: operating_instructions  # meaning of the normal operation indicator lights
  19: troubleshooting         # alarm indicator lights and what to do
  20: troubleshooting         # problem / cause / solution table
  21: troubleshooting         # problem / cause / solution table
  22: specifications          # limited warranty (no warranty type in the format; closing reference page)

washing_machine_samsung_sw75v9w_en.pdf:
  1: cover                    # title, model numbers, registration
  2: product_overview         # features of the machine
  3: safety
  4: safety
  5: safety
  6: cover                    # table of contents
  7: product_overview         # description of parts (callouts around a drawing)
  8: operating_instructions   # checks before washing, caring for garments
  9: operating_instructions   # caring for clothes before washing
  10: operating_instructions  # how to wash, first wash, loading order
  11: operating_instructions  # the control panel's buttons and what each does
  12: programs_settings       # mixed: remaining buttons (operating), then the Fuzzy/Blanket/Wool programs
  13: programs_settings       # Memory/Easy/Quick/Super Clean/Water Saving programs
  14: programs_settings       # Delay Start, Air Turbo, Child Lock functions (options; child lock is operating)
  15: programs_settings       # manual functions: wash/rinse/spin only and their time ranges
  16: installation            # environment, levelling
  17: installation            # connecting the water supply hose
  18: installation            # connecting the drain hose
  19: installation            # mixed: vermin panel (installation), detergent/softener (operating), inlet filter
  20: cleaning_maintenance    # cleaning the filters; earthing precautions at the end
  21: troubleshooting
  22: troubleshooting
  23: troubleshooting         # mixed: troubleshooting table (about 2/3), then the specification table
  24: cover                   # back cover: contact numbers

dishwasher_zanussi_zdln5521_en_de.pdf:
  # Pages 1-22 are the English manual, 23-45 the German one, 46-47 are blank and 48 is the shared back
  # cover (a URL only); those are not labelled.
  1: cover                    # title page (EN/DE index)
  2: safety                   # safety information
  3: safety                   # safety instructions: installation and electrical connection warnings
  4: safety                   # safety instructions: water connection, service, disposal
  5: product_overview         # product description drawing with numbered key
  6: product_overview         # control panel and indicators (ends with programme selection)
  7: programs_settings        # options and programmes overview table
  8: programs_settings        # consumption values, basic settings table
  9: programs_settings        # setting the water softener
  10: programs_settings       # water softener regeneration, rinse aid notification, end sound, AirDry, key tones
  11: programs_settings       # mixed: setting mode (about 60%), then before first use and the salt container
  12: installation            # mixed: filling salt and rinse aid (before first use), then daily use/detergent
  13: operating_instructions  # selecting and starting programmes, delay start, cancel, Auto Off
  14: operating_instructions  # end of programme, hints and tips
  15: cleaning_maintenance    # mixed: loading/unloading baskets (about 1/3), then care and cleaning
  16: cleaning_maintenance    # external cleaning, cleaning the filters
  17: troubleshooting         # mixed: cleaning the spray arm (about 40%), then troubleshooting introduction
  18: troubleshooting
  19: troubleshooting
  20: troubleshooting
  21: troubleshooting         # mixed: troubleshooting table (about 3/4), then technical information
  22: specifications          # technical information (power), EPREL database, environmental concerns
