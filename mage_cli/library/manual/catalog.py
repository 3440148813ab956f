"""Category knowledge for the manual text: safety warnings, installation, care and common faults.

Every category of the library has an entry; unknown categories fall back to `GENERIC`. The text
is plain ASCII/latin-1 so that it survives the PDF core fonts unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class CategoryText:
    """What the manual says about one appliance category beyond its controls."""

    activity: str = "the program"  # subject of "... starts", "... is in progress"
    safety: tuple[str, ...] = ()
    placement: tuple[str, ...] = ()
    first_use: tuple[str, ...] = ()
    cleaning: tuple[str, ...] = ()
    maintenance: tuple[str, ...] = ()
    trouble: tuple[tuple[str, str, str], ...] = ()
    tips: tuple[str, ...] = ()
    heat: bool = True  # the appliance gets hot (cool-down advice)
    fixed: bool = False  # large, installed appliance (no countertop placement advice)


GENERIC_SAFETY = (
    "Read all instructions before using the appliance and keep this manual for future reference.",
    "Check that the mains voltage matches the rating plate before connecting the appliance.",
    "Do not operate the appliance with a damaged cord or plug, after it has malfunctioned or if it has been "
    "dropped or damaged in any way. Have it checked by an authorised service centre.",
    "If the supply cord is damaged, it must be replaced by the manufacturer, its service agent or a similarly "
    "qualified person in order to avoid a hazard.",
    "This appliance can be used by children aged 8 years and above and by persons with reduced physical, "
    "sensory or mental capabilities only if they are supervised or have been instructed in its safe use.",
    "Children shall not play with the appliance. Cleaning and user maintenance shall not be made by children "
    "without supervision.",
    "Do not use the appliance outdoors or for any purpose other than its intended household use.",
    "Unplug the appliance from the socket when it is not in use and before cleaning it.",
    "Never pull the plug out of the socket by the cord; always grip the plug itself.",
    "Do not let the cord hang over the edge of a table or counter or touch hot surfaces.",
    "Do not immerse the cord, plug or main body in water or any other liquid.",
    "Do not attempt to repair the appliance yourself. Repairs must only be carried out by qualified personnel.",
    "Use only accessories recommended by the manufacturer; others may cause fire, electric shock or injury.",
    "Do not operate the appliance by means of an external timer or a separate remote-control system.",
)

UNPACKING = (
    "Remove all packaging materials, stickers and protective film from the appliance.",
    "Check the appliance for transport damage. Do not use it if it is damaged; contact your dealer.",
    "Keep plastic bags and packaging away from children: there is a risk of suffocation.",
    "Check that all accessories listed in this manual are present.",
    "Keep the packaging if you may need to transport the appliance later.",
    "Dispose of the packaging in accordance with local recycling regulations.",
)

COUNTERTOP_ONLY = (
    "Place the appliance on a flat, stable and heat-resistant surface.",
    "Keep the appliance away from the edge of the work surface and out of the reach of children.",
    "Do not let the cord hang over the edge of a table or counter or touch hot surfaces.",
    "Never immerse the main body in water or hold it under running water.",
    "Do not immerse the cord, plug or main body in water or any other liquid.",
)
HEAT_ONLY = ("Let the appliance cool down completely before cleaning it.",)

GENERIC_PLACEMENT = (
    "Place the appliance on a flat, stable and heat-resistant surface.",
    "Keep the appliance away from the edge of the work surface and out of the reach of children.",
    "Do not place the appliance near a gas or electric hob, an open flame or another source of heat.",
    "Make sure the plug remains accessible after installation.",
)

ELECTRICAL = (
    "Connect the appliance only to a correctly installed, earthed socket.",
    "Do not use extension cords or multiple socket adapters.",
    "Make sure the cord is not trapped, kinked or in contact with sharp edges.",
    "The appliance must be protected by a suitable fuse or circuit breaker.",
)

GENERIC_FIRST_USE = (
    "Wipe the appliance with a damp cloth and dry it before first use.",
    "Read the operating instructions in this manual before switching the appliance on for the first time.",
    "A slight odour may occur during the first uses; this is normal and will disappear.",
)

GENERIC_CLEANING = (
    "Always switch the appliance off and unplug it before cleaning.",
    "Let the appliance cool down completely before cleaning it.",
    "Wipe the outside with a soft, damp cloth and a little mild detergent, then dry it.",
    "Do not use abrasive cleaners, scouring pads, solvents or sharp objects; they damage the surface.",
    "Never immerse the main body in water or hold it under running water.",
    "Do not use a steam cleaner.",
)

GENERIC_MAINTENANCE = (
    "Store the appliance in a dry place, out of the reach of children, when it is not in use for a long time.",
    "Check the cord and plug regularly for damage.",
    "Have any repair carried out by an authorised service centre only.",
    "At the end of its life, do not dispose of the appliance with household waste; take it to a collection "
    "point for electrical and electronic equipment.",
)

GENERIC_TROUBLE = (
    ("The appliance does not work at all", "The plug is not inserted or there is no power at the socket",
     "Insert the plug firmly; check the socket with another appliance and check the fuse or circuit breaker"),
    ("The appliance switches off during use", "A safety device has tripped because of overheating",
     "Unplug the appliance, let it cool down for at least 30 minutes and try again"),
    ("Unusual smell during the first uses", "Manufacturing residues are burning off",
     "This is normal and stops after a few uses; ventilate the room"),
)

GENERIC_TIPS = (
    "Select the setting before you start; the table shows every position of each control.",
    "If you are unsure, start with a lower setting and increase it as needed.",
    "The default settings are restored when the appliance is switched off or unplugged.",
)

GENERIC = CategoryText()

CATEGORIES: dict[str, CategoryText] = {
    "microwave": CategoryText(
        activity="cooking",
        safety=(
            "Do not attempt to operate this oven with the door open: open-door operation can result in harmful "
            "exposure to microwave energy. Do not defeat or tamper with the safety interlocks.",
            "Do not place any object between the front face and the door, and do not allow soil or cleaner "
            "residue to accumulate on the sealing surfaces.",
            "Do not operate the oven if the door, the door hinges, the latches or the door seals are damaged.",
            "Liquids and other foods must not be heated in sealed containers since they are liable to explode.",
            "Microwave heating of beverages can result in delayed eruptive boiling; take care when handling the "
            "container and stir liquids before and after heating.",
            "Do not heat eggs in their shell or whole hard-boiled eggs; they may explode even after heating "
            "has ended.",
            "Do not use metal containers, cutlery or dishes with metallic trim; they may cause sparks.",
            "If smoke is emitted, keep the door closed and switch off or unplug the oven to stifle any flames.",
            "The contents of feeding bottles and baby food jars must be stirred or shaken and the temperature "
            "checked before consumption in order to avoid burns.",
        ),
        placement=(
            "Leave at least 20 cm of free space above the oven, 10 cm at the back and 5 cm at each side.",
            "Do not block the ventilation openings; do not place the oven in a cabinet unless it is designed "
            "for building in.",
            "Do not remove the feet from the bottom of the oven.",
        ),
        first_use=(
            "Place the roller ring in the recess at the bottom of the cavity and put the glass turntable on "
            "top, so that it engages with the drive coupling.",
            "Never operate the oven empty. For a first test, heat a cup of water for one minute.",
        ),
        cleaning=(
            "Clean the cavity after use with a damp cloth; food splashes left inside absorb microwave energy.",
            "Remove the turntable and the roller ring and wash them in warm soapy water.",
            "Keep the door seal and the sealing surfaces clean; wipe them with a damp cloth.",
            "To loosen stubborn dirt, heat a cup of water with a little lemon juice for several minutes and "
            "wipe the cavity afterwards.",
            "Do not remove the mica cover inside the cavity.",
        ),
        maintenance=(
            "Check the door and the door seal regularly for damage. Do not use the oven until a damaged door "
            "has been repaired by a qualified technician.",
            "Never remove the outer casing; there is high voltage inside.",
        ),
        trouble=(
            ("Sparks inside the cavity", "Metal objects or dishes with metal trim are in the oven",
             "Remove all metal and use only microwave-safe dishes"),
            ("The turntable does not rotate or is noisy", "The roller ring is dirty or not placed correctly",
             "Clean the roller ring and the cavity floor and place the turntable on the coupling"),
            ("Food is not heated evenly", "The food is too thick or was not stirred",
             "Stir or turn the food halfway through and let it stand for a few minutes"),
        ),
        tips=(
            "Use full power for boiling water and reheating drinks; use lower levels for defrosting and for "
            "delicate food such as sauces.",
            "Cover food with a microwave-safe lid to keep it moist and to avoid splashes.",
            "Let food stand for a minute or two after heating so that the heat spreads evenly.",
        ),
    ),
    "oven": CategoryText(
        activity="cooking",
        safety=(
            "The appliance and its accessible parts become hot during use. Care should be taken to avoid "
            "touching the heating elements.",
            "Use oven gloves when inserting or removing trays and dishes.",
            "Never line the oven floor with aluminium foil and do not place dishes directly on the oven floor.",
            "Fat and oil can catch fire when overheated. Never leave the oven unattended while grilling.",
            "Do not store flammable items in the oven.",
            "Take care when opening the door: hot steam may escape.",
        ),
        placement=(
            "Keep a clearance of at least 10 cm on each side and above the oven for ventilation.",
            "Do not place the appliance under curtains or wall cupboards.",
        ),
        first_use=(
            "Remove all accessories and wash them in warm soapy water.",
            "Heat the empty oven at the highest temperature for about 30 minutes to burn off manufacturing "
            "residues. Ventilate the room while doing so.",
        ),
        cleaning=(
            "Let the oven cool down before cleaning it.",
            "Wash the racks, trays and the crumb tray in warm soapy water.",
            "Clean the inside of the door glass with a soft cloth and a mild detergent.",
            "Do not use oven sprays on the heating elements or on the thermostat sensor.",
        ),
        maintenance=(
            "Check the door seal regularly; a damaged seal lets heat escape.",
            "If the oven lamp fails, have it replaced by a qualified technician.",
        ),
        trouble=(
            ("The food is not cooked evenly", "The oven was not preheated or the shelf position is wrong",
             "Preheat the oven and use the middle shelf position"),
            ("Smoke comes from the oven", "Fat or food residues are burning on the cavity walls",
             "Let the oven cool down and clean the cavity"),
        ),
        tips=(
            "Preheat the oven for about 10 minutes before baking.",
            "Avoid opening the door frequently during baking, as heat escapes.",
        ),
    ),
    "toaster": CategoryText(
        activity="toasting",
        safety=(
            "Bread may burn. Do not use the toaster near or below curtains or other combustible material.",
            "Never insert metal objects such as knives or forks into the toasting slots.",
            "Do not toast bread that has been buttered or covered with toppings.",
            "Do not cover the toaster while it is in use.",
            "If a slice gets stuck, unplug the toaster and let it cool before removing the bread.",
            "Empty the crumb tray regularly; accumulated crumbs can catch fire.",
        ),
        placement=(
            "Keep the toaster at least 30 cm away from walls, cupboards and curtains.",
            "Use the toaster in an upright position only.",
        ),
        first_use=(
            "Run the toaster empty at a medium setting two or three times to burn off manufacturing residues.",
        ),
        cleaning=(
            "Pull out the crumb tray and empty it after every few uses.",
            "Turn the unplugged toaster upside down over a sink and shake it gently to remove loose crumbs.",
            "Never clean the slots with metal objects or a brush that could damage the heating wires.",
        ),
        maintenance=("Store the toaster with the cord wrapped loosely around the cord storage.",),
        trouble=(
            ("The bread is too pale or too dark", "The browning setting does not suit the bread",
             "Choose a higher setting for pale toast and a lower one for dark toast"),
            ("The carriage lever does not stay down", "The toaster is not plugged in",
             "Plug in the toaster; the lever only locks when power is available"),
        ),
        tips=(
            "Use a lower setting for thin slices and for bread that is already dry.",
            "Frozen bread needs a higher setting or the defrost function.",
        ),
    ),
    "air_fryer": CategoryText(
        activity="cooking",
        safety=(
            "Hot air escapes from the air outlet during use. Keep your hands and face away from it.",
            "Never fill the pan with oil or any other liquid; this appliance works with hot air.",
            "The pan and the basket become very hot. Always use the handle and place the pan on a "
            "heat-resistant surface.",
            "Do not cover the air inlet or the air outlet while the appliance is operating.",
            "If dark smoke comes out of the appliance, unplug it immediately and wait until the smoke stops "
            "before you remove the pan.",
            "Do not put food that is too large in the basket; it must not touch the heating element.",
        ),
        placement=(
            "Leave at least 10 cm of free space behind, beside and above the appliance.",
            "Do not place the appliance against a wall or under a wall cupboard.",
        ),
        first_use=(
            "Wash the pan and the basket in hot soapy water and dry them thoroughly.",
            "Run the empty appliance for 10 minutes at 200 degrees to remove manufacturing residues.",
        ),
        cleaning=(
            "Clean the pan and the basket after every use with hot water and a non-abrasive sponge.",
            "Soak the basket in hot soapy water for 10 minutes if food residues stick to it.",
            "Clean the heating element with a soft brush to remove food residues.",
        ),
        maintenance=("Check the basket coating regularly and stop using a basket with a damaged coating.",),
        trouble=(
            ("White smoke comes out of the appliance", "Greasy food is being prepared or fat remains in the pan",
             "Pour off excess fat and clean the pan after every use"),
            ("Fries are not crispy", "The potatoes contain too much water or the basket is overfilled",
             "Dry the fries well, fill the basket less and shake it halfway through"),
        ),
        tips=(
            "Shake the basket halfway through the cooking time for an even result.",
            "Smaller pieces need a slightly shorter cooking time than larger ones.",
        ),
    ),
    "mixer": CategoryText(
        activity="mixing",
        heat=False,
        safety=(
            "Keep hands, hair, clothing, spatulas and other utensils away from the beaters during operation.",
            "Switch the mixer off and unplug it before inserting or removing the beaters, dough hooks or "
            "other attachments.",
            "Never touch moving parts. Wait until the beaters have come to a complete stop.",
            "Do not operate the mixer for longer than the maximum continuous operating time; let it cool down "
            "between uses.",
            "Do not use the mixer with hot liquids above 60 degrees.",
        ),
        placement=("Place the stand mixer on a dry, stable work surface away from the edge.",),
        first_use=("Wash the bowl and all attachments in warm soapy water before first use.",),
        cleaning=(
            "Remove the attachments and wash them in warm soapy water immediately after use.",
            "Wipe the motor housing with a damp cloth only; never immerse it.",
            "Dough hooks and beaters may be cleaned in the dishwasher if this manual says so.",
        ),
        maintenance=("Do not overload the mixer with heavy dough; reduce the quantity if the motor slows down.",),
        trouble=(
            ("The motor slows down or stops", "The dough is too heavy or the mixer is overheated",
             "Reduce the quantity, switch off and let the motor cool down for 15 minutes"),
            ("The attachments cannot be inserted", "The attachments are used in the wrong sockets",
             "Insert each attachment into its matching socket until it clicks"),
        ),
        tips=(
            "Start at the lowest speed to avoid splashing, then increase the speed gradually.",
            "Use the dough hooks for yeast dough and the beaters for cream, egg whites and batter.",
        ),
    ),
    "washing_machine": CategoryText(
        activity="the wash cycle",
        fixed=True,
        safety=(
            "Do not open the door while water is visible in the drum or while the drum is turning.",
            "Remove all objects from pockets: coins, keys and pins can damage the drum and the laundry.",
            "Do not wash items that have been treated with flammable solvents.",
            "The door glass can become hot during high-temperature programmes.",
            "Keep children away from the machine and do not let them play with it or climb into the drum.",
            "Turn off the water tap when the machine is not in use.",
        ),
        placement=(
            "Remove the transport bolts at the back of the machine before first use and keep them for later "
            "transport.",
            "Level the machine by adjusting the feet so that it stands firmly on all four feet.",
            "Connect the inlet hose to a cold water tap and hook the drain hose over a standpipe or sink.",
            "Do not install the machine in a room where the temperature may drop below 0 degrees.",
        ),
        first_use=(
            "Run a cotton programme at 60 degrees without laundry and with a small amount of detergent to "
            "clean the drum and the pipes.",
        ),
        cleaning=(
            "Clean the detergent drawer regularly; pull it out and rinse it under warm water.",
            "Wipe the door seal after each wash and leave the door ajar so that the drum can dry.",
            "Clean the drain pump filter every few months; place a shallow container under it first.",
            "Run a hot programme without laundry once a month to prevent odours.",
        ),
        maintenance=(
            "Check the inlet and drain hoses regularly for cracks and kinks.",
            "Clean the filter in the inlet hose if the machine fills slowly.",
        ),
        trouble=(
            ("The machine does not fill with water", "The water tap is closed or the inlet hose is kinked",
             "Open the tap and straighten the inlet hose"),
            ("The machine does not drain or spin", "The drain filter or the drain hose is blocked",
             "Clean the drain pump filter and check the drain hose"),
            ("The machine vibrates strongly during spinning",
             "The transport bolts were not removed or the machine is not level",
             "Remove the transport bolts and adjust the feet"),
        ),
        tips=(
            "Sort laundry by colour and fabric type and follow the care labels.",
            "Do not overload the drum; leave a hand's width of space above the laundry.",
        ),
    ),
    "ice_maker": CategoryText(
        activity="ice making",
        heat=False,
        safety=(
            "Use only drinking water in the water reservoir.",
            "Do not tilt the ice maker by more than 45 degrees, and wait 2 hours after transport before "
            "switching it on so that the refrigerant can settle.",
            "This appliance contains a flammable refrigerant. Do not damage the refrigerant circuit and keep "
            "open flames away.",
            "Do not use the ice scoop or your hands to reach into the ice maker while it is operating.",
            "Do not put anything other than water in the reservoir.",
        ),
        placement=(
            "Leave at least 15 cm of space around the ice maker for ventilation.",
            "Keep the ice maker out of direct sunlight and away from sources of heat.",
        ),
        first_use=(
            "Clean the reservoir, the ice basket and the scoop with warm water and a little mild detergent.",
            "Discard the first batches of ice.",
        ),
        cleaning=(
            "Empty the reservoir and the ice basket and wipe them dry when the ice maker is not in use.",
            "Clean the reservoir with a solution of water and vinegar once a month and rinse thoroughly.",
        ),
        maintenance=("Drain all water through the drain plug before storing the ice maker.",),
        trouble=(
            ("No ice is made", "The water level in the reservoir is too low",
             "Fill the reservoir up to the MAX mark"),
            ("The ice cubes stick together", "The ice basket is full or the room is too warm",
             "Empty the ice basket regularly and shake the cubes apart"),
        ),
        tips=(
            "Use chilled water to speed up the first cycles.",
            "Choose small cubes for drinks and large cubes when you need the ice to last longer.",
        ),
    ),
    "rice_cooker": CategoryText(
        activity="cooking",
        safety=(
            "Steam escapes from the steam vent during cooking. Do not put your hands or face over the vent.",
            "Always use the inner pot; never put rice or water directly into the housing.",
            "Do not fill the inner pot above the highest water mark.",
            "Do not open the lid during cooking; hot steam and water may escape.",
            "Make sure the outside of the inner pot and the heating plate are dry and clean before cooking.",
        ),
        placement=("Place the rice cooker away from walls and cupboards so that the steam can escape freely.",),
        first_use=("Wash the inner pot, the steam basket and the spatula in warm soapy water.",),
        cleaning=(
            "Remove the inner pot and wash it with a soft sponge; do not use metal utensils on the non-stick "
            "coating.",
            "Remove and clean the steam vent cap and the inner lid after each use.",
            "Wipe the heating plate with a damp cloth; remove any grains of rice.",
        ),
        maintenance=("Replace the inner pot if the non-stick coating is scratched or peeling.",),
        trouble=(
            ("The rice is too hard", "Too little water was added",
             "Add water according to the marks in the inner pot"),
            ("The rice is burnt at the bottom", "The heating plate is dirty or the pot is not seated properly",
             "Clean the heating plate and turn the pot slightly to seat it"),
        ),
        tips=(
            "Rinse the rice until the water runs clear before cooking.",
            "Use the measuring cup supplied with the appliance and the water marks in the inner pot.",
        ),
    ),
    "hot_pot": CategoryText(
        activity="heating",
        safety=(
            "The pot, the lid and the contents become very hot. Use the handles and keep children away.",
            "Never operate the hot pot empty.",
            "Do not fill the pot above the MAX mark; boiling liquid may overflow.",
            "Place the hot pot on the table before filling it and do not move it while it contains hot food.",
            "Keep the cord away from where people sit or walk around the table.",
        ),
        placement=("Use the hot pot on a stable, heat-resistant table away from the table edge.",),
        first_use=("Boil water in the pot once and discard it before preparing food.",),
        cleaning=(
            "Let the pot cool completely, empty it and wash the inside with warm soapy water.",
            "Wipe the base with a damp cloth; never immerse the base or the control unit.",
        ),
        maintenance=("Remove scale deposits with a solution of water and vinegar.",),
        trouble=(
            ("The contents do not get hot", "The temperature setting is too low",
             "Turn the control to a higher setting"),
            ("Liquid boils over", "The pot is too full or the setting is too high",
             "Reduce the level and choose a lower setting"),
        ),
        tips=("Bring the broth to the boil on a high setting, then reduce it to keep it simmering.",),
    ),
    "blender": CategoryText(
        activity="blending",
        heat=False,
        safety=(
            "The blades are very sharp. Handle them with care when emptying the jar and when cleaning.",
            "Never put your hands or utensils into the jar while the blender is connected to the power supply.",
            "Always place the lid firmly on the jar before blending.",
            "Do not blend hot liquids above 60 degrees; pressure may build up and the lid may fly off.",
            "Wait until the blades have stopped completely before removing the jar from the base.",
            "Do not operate the blender empty.",
        ),
        placement=("Place the motor base on a dry, level surface; make sure the rubber feet are clean.",),
        first_use=("Wash the jar, the lid and the blade assembly in warm soapy water and rinse well.",),
        cleaning=(
            "For quick cleaning, fill the jar half with warm water and a drop of washing-up liquid and run "
            "the blender for a few seconds, then rinse.",
            "Clean the blade assembly with a brush; never touch the blades with your fingers.",
            "Wipe the motor base with a damp cloth.",
        ),
        maintenance=("Check the sealing ring of the blade assembly and replace it if it is damaged.",),
        trouble=(
            ("The blender does not start", "The jar or the lid is not fitted correctly",
             "Fit the jar on the base and close the lid until it locks"),
            ("The ingredients are not blended evenly", "The jar is overfilled or there is too little liquid",
             "Reduce the quantity or add some liquid"),
        ),
        tips=(
            "Put liquids in the jar first, then soft ingredients and finally ice or frozen fruit.",
            "Use the pulse function for short bursts when chopping.",
        ),
    ),
    "coffee_machine": CategoryText(
        activity="brewing",
        safety=(
            "Hot water and steam come out of the spout and the steam wand. Keep your hands away from them.",
            "Never remove the filter holder or open the brewing unit during brewing.",
            "Fill the water tank with fresh cold water only; never use milk or other liquids.",
            "Do not operate the machine without water in the tank.",
            "The hot plate and the outlets remain hot for a while after use.",
        ),
        placement=("Place the machine on a flat surface at least 10 cm from the wall.",),
        first_use=(
            "Rinse the water tank and fill it with fresh water.",
            "Run two tank fillings of water through the machine without coffee to rinse the system.",
        ),
        cleaning=(
            "Empty the drip tray and the grounds container daily.",
            "Rinse the filter holder and the filter after each use.",
            "Clean the steam wand immediately after frothing milk by letting out steam and wiping it.",
        ),
        maintenance=(
            "Descale the machine regularly, depending on the water hardness, with a suitable descaler.",
            "Change the water filter as recommended to reduce scale deposits.",
        ),
        trouble=(
            ("Coffee runs out slowly or not at all", "The coffee is ground too finely or the machine is scaled",
             "Use a coarser grind and descale the machine"),
            ("The coffee is not hot enough", "The cups were cold", "Preheat the cups with hot water"),
        ),
        tips=("Use freshly ground coffee for the best aroma.", "Preheat the cups for hotter coffee."),
    ),
    "kettle": CategoryText(
        activity="boiling",
        safety=(
            "Only use the kettle with its own power base, and only to heat water.",
            "Do not fill the kettle above the MAX mark or below the MIN mark; boiling water may splash out.",
            "Make sure the lid is closed while the water is boiling. Do not open the lid while the water is "
            "hot.",
            "Beware of steam escaping from the spout and the lid.",
            "Lift the kettle off its base before filling or emptying it.",
            "The outside of the kettle becomes hot; hold it by the handle only.",
        ),
        placement=("Place the power base on a flat, dry surface away from the edge of the work surface.",),
        first_use=("Fill the kettle up to the MAX mark, boil the water and discard it. Repeat this twice.",),
        cleaning=(
            "Wipe the outside of the kettle and the base with a damp cloth.",
            "Remove the limescale filter at the spout and rinse it under running water.",
        ),
        maintenance=(
            "Descale the kettle regularly with vinegar or a descaling agent; rinse thoroughly afterwards.",
        ),
        trouble=(
            ("The kettle switches off before the water boils", "Scale deposits on the heating element",
             "Descale the kettle"),
            ("The kettle does not switch on", "The kettle is empty or the dry-boil protection has tripped",
             "Fill the kettle with water and let it cool down for a few minutes"),
        ),
        tips=("Boil only as much water as you need to save energy.",),
    ),
    "bread_machine": CategoryText(
        activity="the baking programme",
        safety=(
            "The bread pan, the kneading paddle and the bread are very hot at the end of the programme. Use "
            "oven gloves.",
            "Do not open the lid during the baking phase.",
            "Do not put ingredients directly into the baking chamber; always use the bread pan.",
            "Never remove the bread pan while the programme is running.",
            "Keep at least 10 cm of space around the appliance during operation.",
        ),
        placement=("Do not place the bread machine on a hot surface or near a heat source.",),
        first_use=("Run the bake programme empty for 10 minutes with the lid open to remove residues.",),
        cleaning=(
            "Remove the bread pan and the kneading paddle and wash them in warm soapy water.",
            "If the paddle sticks, fill the pan with warm water for 30 minutes to loosen it.",
            "Wipe the baking chamber with a damp cloth once it has cooled down.",
        ),
        maintenance=("Do not use metal utensils that may damage the non-stick coating of the pan.",),
        trouble=(
            ("The bread has not risen", "Too little yeast or the yeast touched salt or liquid",
             "Measure the yeast carefully and put it in the hollow of the flour"),
            ("The bread collapsed", "Too much liquid or yeast", "Reduce the liquid and the yeast slightly"),
        ),
        tips=("Add the ingredients in the order given in the recipe: liquids first, yeast last.",),
    ),
    "deep_fryer": CategoryText(
        activity="frying",
        safety=(
            "Hot oil can cause severe burns. Never move the fryer while the oil is hot.",
            "Never pour water into hot oil and never put wet food into the fryer.",
            "In case of fire, unplug the fryer and cover it with the lid or a fire blanket. Never use water.",
            "Do not fill oil above the MAX mark or below the MIN mark.",
            "Lower the basket slowly to avoid splashes of hot oil.",
            "Change the oil regularly; old oil can catch fire more easily.",
        ),
        placement=("Place the fryer out of reach of children and away from curtains and cupboards.",),
        first_use=("Wash the basket and the oil container with hot soapy water and dry them carefully.",),
        cleaning=(
            "Let the oil cool completely before emptying the fryer.",
            "Wash the basket, the oil container and the lid in hot soapy water.",
            "Replace the grease filter in the lid when it becomes saturated.",
        ),
        maintenance=("Filter the oil after use and store it in a closed container.",),
        trouble=(
            ("The oil foams or overflows", "The food is wet or the oil is old",
             "Dry the food well and change the oil"),
            ("The food is not crispy", "The oil temperature is too low or the basket is overfilled",
             "Wait until the oil has reached the temperature and fry smaller portions"),
        ),
        tips=("Fry small portions at a time so that the oil stays hot.",),
    ),
    "dishwasher": CategoryText(
        activity="the wash programme",
        fixed=True,
        safety=(
            "Knives and other sharp utensils must be loaded with their points down or placed horizontally.",
            "Do not open the door while the programme is running; hot steam may escape.",
            "Keep detergents and rinse aid out of reach of children.",
            "Do not sit or stand on the open door or on the racks.",
            "Wash only items that are marked dishwasher-safe.",
        ),
        placement=(
            "Connect the inlet hose to a cold water tap and the drain hose to the sink trap or a standpipe.",
            "Level the dishwasher using the adjustable feet.",
        ),
        first_use=(
            "Fill the salt container with dishwasher salt and water before the first programme.",
            "Fill the rinse aid dispenser.",
        ),
        cleaning=(
            "Clean the filters at the bottom of the tub regularly under running water.",
            "Wipe the door seal and the edge of the door with a damp cloth.",
            "Check that the spray arm nozzles are not blocked.",
        ),
        maintenance=("Refill salt and rinse aid when the indicator lights come on.",),
        trouble=(
            ("The dishes are not clean", "The racks are overloaded or the filters are blocked",
             "Load the racks less densely and clean the filters"),
            ("White film on glasses", "Not enough rinse aid or salt", "Refill rinse aid and salt"),
        ),
        tips=("Scrape off food remains before loading; rinsing is not necessary.",),
    ),
    "clothes_dryer": CategoryText(
        activity="the drying programme",
        fixed=True,
        safety=(
            "Clean the lint filter after every drying cycle; accumulated lint is a fire hazard.",
            "Do not dry items that have been cleaned with flammable solvents or that are stained with oil.",
            "Do not dry foam rubber, rubber-backed items or shower caps.",
            "Never stop the dryer before the end of the cycle unless all items are removed quickly and "
            "spread out to dissipate the heat.",
            "Keep children and pets away from the open drum.",
        ),
        placement=(
            "Make sure that the air can circulate freely around the dryer; do not install it behind a "
            "lockable door.",
            "Install the dryer in a room with a temperature between 5 and 35 degrees.",
        ),
        first_use=("Wipe the drum with a damp cloth before the first drying cycle.",),
        cleaning=(
            "Clean the lint filter after each cycle.",
            "Empty the water container after each cycle (condenser dryers).",
            "Clean the heat exchanger regularly as described on the door.",
        ),
        maintenance=("Have the exhaust duct checked for blockages once a year.",),
        trouble=(
            ("The laundry is still damp", "The lint filter is blocked or the drum was overloaded",
             "Clean the lint filter and dry smaller loads"),
            ("The dryer stops during the cycle", "The water container is full",
             "Empty the water container and restart"),
        ),
        tips=("Spin the laundry at a high speed in the washing machine to shorten the drying time.",),
    ),
    "refrigerator": CategoryText(
        activity="cooling",
        heat=False,
        fixed=True,
        safety=(
            "This appliance contains a flammable refrigerant. Do not damage the refrigerant circuit.",
            "Do not store explosive substances such as aerosol cans with flammable propellant in the "
            "appliance.",
            "Do not use electrical appliances inside the food storage compartments.",
            "Do not use mechanical devices or sharp objects to accelerate defrosting.",
            "Keep the ventilation openings free of obstruction.",
        ),
        placement=(
            "Wait at least 2 hours after transport before switching the appliance on.",
            "Keep at least 5 cm of space above and behind the appliance for ventilation.",
            "Do not install the appliance in direct sunlight or next to an oven or radiator.",
        ),
        first_use=(
            "Clean the interior with lukewarm water and a little bicarbonate of soda.",
            "Let the appliance run for several hours before putting food inside.",
        ),
        cleaning=(
            "Switch off the appliance and remove all food before cleaning.",
            "Wash shelves and drawers in lukewarm soapy water.",
            "Clean the defrost water drain hole at the back of the fridge compartment regularly.",
        ),
        maintenance=(
            "Defrost the freezer when the ice layer is thicker than about 5 mm.",
            "Clean the condenser at the back with a brush once a year.",
        ),
        trouble=(
            ("The appliance is not cold enough", "The door is opened often or the setting is too warm",
             "Keep the door closed and choose a colder setting"),
            ("Water on the floor of the fridge", "The defrost water drain is blocked",
             "Clean the drain hole"),
        ),
        tips=("Let hot food cool down before putting it into the appliance.",),
    ),
    "induction_cooktop": CategoryText(
        activity="cooking",
        fixed=True,
        safety=(
            "The cooking zones remain hot after use. Do not touch them while the residual heat indicator is "
            "lit.",
            "Do not place metal objects such as knives, forks, spoons and lids on the cooktop surface.",
            "Persons with a pacemaker should consult their doctor before using an induction cooktop.",
            "If the glass surface is cracked, switch off the appliance to avoid the possibility of electric "
            "shock.",
            "Never leave cooking with fat or oil unattended; it can catch fire.",
            "Do not use the cooktop as a work surface or for storage.",
        ),
        placement=("The cooktop must be installed and connected by a qualified electrician.",),
        first_use=("Clean the glass surface with a damp cloth and a glass-ceramic cleaner.",),
        cleaning=(
            "Clean the cooktop after each use once it has cooled down.",
            "Remove sugar and melted plastic immediately with a scraper while the surface is still warm.",
            "Do not use abrasive sponges that could scratch the glass.",
        ),
        maintenance=("Use only cookware with a magnetic base that is suitable for induction.",),
        trouble=(
            ("A cooking zone does not heat", "The cookware is not suitable for induction",
             "Use cookware with a magnetic base"),
            ("A humming noise during cooking", "This is normal with some cookware at high power",
             "No action is required"),
        ),
        tips=("Use a pan that matches the size of the cooking zone.",),
    ),
    "slow_cooker": CategoryText(
        activity="cooking",
        safety=(
            "The pot, the lid and the base become hot during use. Use oven gloves when handling them.",
            "Never operate the slow cooker without the cooking pot in place.",
            "Do not place the hot cooking pot on a cold or wet surface; it could crack.",
            "Thaw frozen meat before cooking it in the slow cooker.",
            "Do not fill the pot above the MAX mark.",
        ),
        placement=("Leave enough space around the slow cooker so that the heat can dissipate.",),
        first_use=("Wash the ceramic pot and the glass lid in warm soapy water.",),
        cleaning=(
            "Let the pot cool down before washing it; sudden temperature changes can crack the ceramic.",
            "Wipe the inside of the base with a damp cloth; never pour water into the base.",
        ),
        maintenance=("Check the ceramic pot for cracks regularly and do not use it if it is damaged.",),
        trouble=(
            ("The food is not cooked at the end of the time", "The setting was too low or the lid was lifted",
             "Use the higher setting and avoid lifting the lid during cooking"),
        ),
        tips=(
            "Each time the lid is lifted, add about 15 minutes to the cooking time.",
            "Fill the pot at least halfway for the best results.",
        ),
    ),
    "air_purifier": CategoryText(
        activity="purification",
        heat=False,
        safety=(
            "Do not insert fingers or objects into the air inlet or outlet.",
            "Do not use the purifier in rooms with high humidity such as bathrooms.",
            "Never operate the purifier without its filters in place.",
            "Do not sit on the purifier or place objects on top of it.",
            "Do not use the purifier near gas appliances or open flames.",
        ),
        placement=(
            "Place the purifier on a flat surface at least 30 cm from walls and furniture.",
            "Close windows and doors in the room for the best cleaning effect.",
        ),
        first_use=("Remove the plastic wrapping from the filters before first use and reinsert them.",),
        cleaning=(
            "Vacuum the pre-filter every two weeks.",
            "Wipe the air quality sensor opening with a dry cotton bud.",
            "Wipe the housing with a dry, soft cloth.",
        ),
        maintenance=("Replace the main filter when the filter indicator lights up or at least once a year.",),
        trouble=(
            ("The air flow is weak", "The filters are dirty", "Clean the pre-filter or replace the filter"),
            ("An unusual odour", "The filter is saturated", "Replace the filter"),
        ),
        tips=("Use the highest fan speed for a few minutes to clean the air quickly, then reduce it.",),
    ),
    "electric_fan": CategoryText(
        activity="operation",
        heat=False,
        safety=(
            "Do not insert fingers, pencils or other objects through the guard while the fan is running.",
            "Never operate the fan without the guard fully assembled.",
            "Place the fan on a stable surface so that it cannot tip over.",
            "Do not use the fan near water, in a bathroom or in the rain.",
            "Keep curtains, clothes and hair away from the fan.",
        ),
        placement=("Assemble the base, the stand and the guard as shown before connecting the fan.",),
        first_use=("Check that the guard clips are closed and the blade is fixed firmly.",),
        cleaning=(
            "Unplug the fan, remove the front guard and wipe the blades with a damp cloth.",
            "Clean the guards with a soft brush or a vacuum cleaner.",
        ),
        maintenance=("Do not lubricate the motor; it is permanently lubricated.",),
        trouble=(
            ("The fan does not oscillate", "The oscillation is switched off",
             "Switch on the oscillation function"),
            ("The fan is noisy", "The blade is loose or the guard is not fixed",
             "Tighten the blade and close the guard clips"),
        ),
        tips=("Use the lowest speed at night for a quiet, gentle breeze.",),
    ),
    "waffle_maker": CategoryText(
        activity="baking",
        safety=(
            "The baking plates and the outer surfaces become very hot. Use the handle only.",
            "Steam escapes from the sides while baking. Keep your hands away from the gap between the plates.",
            "Do not use metal utensils to remove the waffles; use wooden or heat-resistant plastic tools.",
            "Close the appliance only gently; do not press the lid down.",
        ),
        placement=("Place the waffle maker on a heat-resistant surface with space around it.",),
        first_use=(
            "Brush the baking plates lightly with oil and heat the closed appliance for 10 minutes to remove "
            "residues.",
        ),
        cleaning=(
            "Unplug the appliance and let it cool down with the lid open.",
            "Wipe the baking plates with kitchen paper or a damp cloth; do not immerse the appliance.",
            "Remove batter residues with a soft brush.",
        ),
        maintenance=("Store the appliance closed and upright if it has a locking clip.",),
        trouble=(
            ("The waffles stick to the plates", "The plates were not greased or were not hot enough",
             "Grease the plates lightly and wait until the ready light comes on"),
            ("The waffles are too pale", "The baking time was too short", "Bake the waffles a little longer"),
        ),
        tips=("Fill the lower plate so that the batter just covers it; too much batter overflows.",),
    ),
}


def suits(text: str, cat: CategoryText) -> bool:
    """False for generic advice that does not fit the category (countertop advice for a fixed one...)."""
    return not ((cat.fixed and text in COUNTERTOP_ONLY) or (not cat.heat and text in HEAT_ONLY))


def category_text(category: str) -> CategoryText:
    """The category's manual text, or the generic fallback for an unknown category."""
    return CATEGORIES.get(category, GENERIC)
