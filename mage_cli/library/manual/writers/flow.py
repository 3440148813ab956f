"""Flowing sections of text over the pages of one page type, by text size."""

from __future__ import annotations

from mage_cli.library.manual.blocks import Block, Heading, Items, Table, block_lines

Section = tuple[str, list[Block]]  # (heading text or "", blocks under it)


def distribute(sections: list[Section], count: int) -> list[list[Block]]:
    """Spread sections (heading + blocks) over `count` pages, splitting long lists, by text size."""
    units: list[tuple[str, Block, int]] = []
    for heading, blocks in sections:
        for block in blocks:
            if isinstance(block, Items) and count > 1 and len(block.items) > 3:
                for start in range(0, len(block.items), 2):
                    part = Items(block.items[start:start + 2], block.marker)
                    units.append((heading, part, sum(len(t) for t in part.items)))
            elif isinstance(block, Table) and count > 1 and len(block.rows) > 2:
                for start in range(0, len(block.rows), 2):
                    part_t = Table(block.header, block.rows[start:start + 2], block.widths)
                    units.append((heading, part_t, sum(len(" ".join(r)) for r in part_t.rows)))
            else:
                size = sum(len(line) for line in block_lines(block))
                units.append((heading, block, size))
    total = sum(max(u[2], 40) for u in units) or 1
    pages: list[list[tuple[str, Block]]] = [[] for _ in range(max(count, 1))]
    acc = 0
    for heading, block, size in units:
        index = min(int(acc * count / total), count - 1)
        pages[index].append((heading, block))
        acc += max(size, 40)
    out: list[list[Block]] = []
    for chunk in pages:
        blocks: list[Block] = []
        current = None
        for heading, block in chunk:
            if heading != current:
                if heading:
                    blocks.append(Heading(heading))
                current = heading
            if blocks and isinstance(block, Items) and isinstance(blocks[-1], Items) and \
                    blocks[-1].marker == block.marker:
                prev = blocks.pop()
                assert isinstance(prev, Items)
                block = Items(prev.items + block.items, block.marker)
            elif blocks and isinstance(block, Table) and isinstance(blocks[-1], Table) and \
                    blocks[-1].header == block.header:
                prev_t = blocks.pop()
                assert isinstance(prev_t, Table)
                block = Table(block.header, prev_t.rows + block.rows, block.widths)
            blocks.append(block)
        out.append(blocks)
    return out
